# Runs one fault scenario's short batch afresh: hycar batch resumes the runs it finds already
# finished in its output directory, which would judge another build's runs.
# -DHYCAR=<hycar executable> -DSCENARIO=<ini> -DOUT=<directory>
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${HYCAR}" batch "${SCENARIO}" --runs 3 --jobs 1 -o "${OUT}"
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "hycar batch ${SCENARIO}: exit ${result}")
endif()
