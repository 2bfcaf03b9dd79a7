# Writes OUT, a header defining TRUSSMORPH_GIT_DESCRIBE as the source tree's `git describe`, and
# rewrites it only when that changed. Run at build time (bench/CMakeLists.txt), so that a bench
# built incrementally names the commit it was built from, not the one CMake was configured at.
#   cmake -DGIT=/usr/bin/git -DSRC=<source dir> -DOUT=<header> -P cmake/GitDescribe.cmake
set(describe "")
if(GIT)
  execute_process(COMMAND ${GIT} describe --always --dirty --tags
                  WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE describe
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT describe)
  set(describe "unknown")
endif()
set(text "// Generated at build time by cmake/GitDescribe.cmake.\n#pragma once\n#define TRUSSMORPH_GIT_DESCRIBE \"${describe}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
