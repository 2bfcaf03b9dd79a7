trussmorph_add_test(viewer_tests
  SOURCES
    base64_test.cpp
    view_cli_test.cpp
  LIBS trussmorph_viewer)

# The page in a real browser (browser_test.py): headless Chromium, Release only -- the page's bytes
# do not depend on the build type and Chromium is not instrumented (docs/decisions.md, #12 viewer).
if(NOT TRUSSMORPH_SANITIZE)
  find_program(TRUSSMORPH_CHROMIUM chromium)
  if(NOT TRUSSMORPH_CHROMIUM)
    set(TRUSSMORPH_CHROMIUM chromium)  # the tests then fail saying so; setup.sh installs it
  endif()
  function(viewer_browser_test case sentence)
    add_test(NAME "viewer browser: ${sentence}"
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                     --trussmorph $<TARGET_FILE:trussmorph> --chromium ${TRUSSMORPH_CHROMIUM}
                     --work ${CMAKE_BINARY_DIR}/viewer-browser/${case} ${case})
    set_tests_properties("viewer browser: ${sentence}" PROPERTIES TIMEOUT 300 RESOURCE_LOCK chromium)
  endfunction()
  viewer_browser_test(builtin-trace "the G1-G3 K=4 page loads from file:// with no console message or request and stateAt agrees with the trace at 24 times")
  viewer_browser_test(random-trace "a random 1k-bar K=4 page is ready within 5 s and stateAt agrees with the trace at 24 times")
  viewer_browser_test(plan-mode "the G2-G5 plan-mode page agrees with the plan's moves at 26 times")
  viewer_browser_test(screenshots "screenshots of trace mode and plan mode are not blank (kept in viewer-browser/screenshots)")
endif()
