# The build id a firmware reports in HELLO: the commit it was built from (configure time), so a
# host can name it; 0 outside a git checkout.
function(radbake_build_id target)
  execute_process(COMMAND git rev-parse --short=8 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git)
  if(NOT _git EQUAL 0 OR NOT _commit MATCHES "^[0-9a-f]+$")
    set(_commit 0)
  endif()
  target_compile_definitions(${target} PRIVATE RADBAKE_BUILD_ID=0x${_commit}u)
endfunction()
