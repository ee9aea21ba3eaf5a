# Browser end-to-end tests of the dashboard (web/): node --test driving Debian's headless
# Chromium through playwright-core against a real minderd. Skipped (return code 77) when node,
# tests/web/node_modules (npm ci --prefix tests/web) or /usr/bin/chromium is missing.
# Screenshots of each run land in ${CMAKE_BINARY_DIR}/web-screenshots.
find_program(MINDER_NODE node)
set(MINDER_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium used by the browser tests")

if(MINDER_NODE)
  add_test(NAME web_dashboard COMMAND ${MINDER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs)
else()
  add_test(NAME web_dashboard COMMAND sh -c "echo 'SKIP: node is not installed (apt-get install nodejs npm)'; exit 77")
endif()
set_tests_properties(web_dashboard PROPERTIES
  LABELS web
  SKIP_RETURN_CODE 77
  TIMEOUT 600
  # One browser, one minderd at a time; mostly waiting, but not to be squeezed by parallel suites.
  RUN_SERIAL TRUE
  ENVIRONMENT "MINDERD=$<TARGET_FILE:minderd>;MINDER_CHROMIUM=${MINDER_CHROMIUM};MINDER_WEB_SCREENSHOTS=${CMAKE_BINARY_DIR}/web-screenshots")
