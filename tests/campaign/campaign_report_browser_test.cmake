# Browser test of a campaign's report.html: a plan-only campaign of two built-in worlds, two
# configurations and two seeds, run with its last task left out (so it is missing), merged, and
# checked in headless Chromium against results.csv (report/test/check_campaign_report.mjs). Then
# the check must fail on a results.csv with one failure row removed and on a page without plots.
# Run with cmake -P and -DMARSUPIAL=<exe> -DNODE=<node> -DCHECKER=<.mjs> -DDIR=<folder>.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(WRITE ${DIR}/campaign.yaml [=[time_limit: 60
seeds: [0, 1]
maps: [corridor, room]
configurations:
  - name: rrtstar
    planner: rrtstar
    set: {planner.stop_rule: iterations, planner.iterations: 400}
  - name: rrtconnect
    planner: rrtconnect
    set: {planner.stop_rule: iterations, planner.iterations: 400, optimizer.enabled: false}
]=])
set(out ${DIR}/out)
execute_process(COMMAND ${MARSUPIAL} campaign run-task ${DIR}/campaign.yaml --index 0-6 -o ${out}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "marsupial campaign run-task exited with ${status}")
endif()
execute_process(COMMAND ${MARSUPIAL} campaign merge ${out} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "marsupial campaign merge exited with ${status}")
endif()
foreach(name results.csv report.html)
  if(NOT EXISTS ${out}/${name})
    message(FATAL_ERROR "the campaign folder lacks ${name}")
  endif()
endforeach()
set(plots planning_time,optimization_time,uav_length,ugv_length,duration,clearance_uav)
string(APPEND plots ,clearance_tether,tether_length_max,sim_clearance_tether,catenary_deviation_max)

execute_process(
  COMMAND ${NODE} ${CHECKER} ${out}/report.html ${out}/results.csv ${DIR}/report.png --plots ${plots}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the campaign report did not pass the browser check (status ${status})")
endif()
message(STATUS "screenshot: ${DIR}/report.png")

# Fails the test unless the checker fails on PAGE against CSV with a message matching PATTERN.
function(expect_check_fails page csv pattern what)
  execute_process(
    COMMAND ${NODE} ${CHECKER} ${page} ${csv} ${DIR}/broken.png --plots ${plots}
    RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(status EQUAL 0 OR NOT errors MATCHES "${pattern}")
    message(FATAL_ERROR "the check passed ${what}:\n${errors}")
  endif()
endfunction()

# The check fails when results.csv has one failure fewer than the page (the missing task's row)...
file(STRINGS ${out}/results.csv lines)
set(fewer "")
set(removed FALSE)
foreach(line IN LISTS lines)
  if(NOT removed AND line MATCHES ",missing,")
    set(removed TRUE)
  else()
    string(APPEND fewer "${line}\n")
  endif()
endforeach()
if(NOT removed)
  message(FATAL_ERROR "results.csv has no missing task")
endif()
file(WRITE ${DIR}/fewer_failures.csv "${fewer}")
expect_check_fails(${out}/report.html ${DIR}/fewer_failures.csv
                   "failure table has [0-9]+ rows, results.csv has"
                   "a results.csv without one failure row")

# ... and when the page draws no box plots.
file(READ ${out}/report.html page)
string(REPLACE "\"plots\":[" "\"plots\":[],\"unplotted\":[" page "${page}")
file(WRITE ${DIR}/no_plots.html "${page}")
expect_check_fails(${DIR}/no_plots.html ${out}/results.csv "plot planning_time missing"
                   "a page without box plots")
