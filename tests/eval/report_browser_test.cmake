# Browser test of report.html: `marsupial run` on the default built-in world, then headless
# Chromium (report/test/check_report.mjs) checks that the page draws without errors.
# Run with cmake -P and -DMARSUPIAL=<exe> -DNODE=<node> -DCHECKER=<check_report.mjs> -DDIR=<folder>.
file(REMOVE_RECURSE ${DIR})
execute_process(COMMAND ${MARSUPIAL} run -o ${DIR}/run RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "marsupial run exited with ${status}")
endif()
foreach(name config.yaml plan.yaml plan.json mission.yaml summary.json uav.csv ugv.csv tether.csv
        events.csv metrics.json report.html)
  if(NOT EXISTS ${DIR}/run/${name})
    message(FATAL_ERROR "the run folder lacks ${name}")
  endif()
endforeach()
execute_process(
  COMMAND ${NODE} ${CHECKER} ${DIR}/run/report.html ${DIR}/report.png
          --graphs uav_pos,ugv_pos,uav_vel,ugv_vel,tether_len,min_dist,cat_error,cat_deviation,tension_uav
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the report did not pass the browser check (status ${status})")
endif()
message(STATUS "screenshot: ${DIR}/report.png")
