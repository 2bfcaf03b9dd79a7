# Shell tests of experiments/slurm/sweep.sbatch (docs/cluster.md).

# The script with Slurm's array variables faked: cheap, in every preset.
add_test(NAME "sweep.sbatch: an array task's shard comes from the array's range, or from the shard count when a task is resubmitted alone"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_sbatch_test.sh $<TARGET_FILE:trussmorph> ${PROJECT_SOURCE_DIR})
set_tests_properties("sweep.sbatch: an array task's shard comes from the array's range, or from the shard count when a task is resubmitted alone"
                     PROPERTIES TIMEOUT 120)

# A real single-node Slurm, about 90 s: registered once, in the Release build only (docs/decisions.md, #13).
if(NOT TRUSSMORPH_SANITIZE)
  set(slurm_cluster_test "slurm-cluster: a job-array sweep under a real single-node Slurm merges to the unsharded runs, through a killed task resubmitted, a requeued task and an early merge")
  add_test(NAME "${slurm_cluster_test}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:trussmorph> ${PROJECT_SOURCE_DIR})
  # COST: started first, so that its waits on the scheduler overlap with the other tests.
  set_tests_properties("${slurm_cluster_test}" PROPERTIES TIMEOUT 600 COST 1000)
endif()
