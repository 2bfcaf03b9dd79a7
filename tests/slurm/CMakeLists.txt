# Shell tests of experiments/slurm/sweep.sbatch (docs/cluster.md).

# The script with Slurm's array variables faked: cheap, in every preset.
add_test(NAME "sweep.sbatch: an array task's shard comes from the array's range, or from the shard count when a task is resubmitted alone"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_sbatch_test.sh $<TARGET_FILE:trussmorph> ${PROJECT_SOURCE_DIR})
set_tests_properties("sweep.sbatch: an array task's shard comes from the array's range, or from the shard count when a task is resubmitted alone"
                     PROPERTIES TIMEOUT 120)
