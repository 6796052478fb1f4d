# cmake -DFLATTEN=tool -DVALIDATOR=glslangValidator -DSHADER=file -DINCLUDE_DIRS=dir
#       -DOUTPUT=flattened-file -P check_glsl.cmake
# Flattens SHADER with the truelight loader, then validates the result with glslangValidator
# (stage from the extension). The flattened file stays behind for inspection.
execute_process(COMMAND ${FLATTEN} ${SHADER} ${INCLUDE_DIRS} OUTPUT_FILE ${OUTPUT}
                ERROR_VARIABLE flatten_error RESULT_VARIABLE flatten_result)
if(NOT flatten_result EQUAL 0)
  message(FATAL_ERROR "flattening ${SHADER} failed: ${flatten_error}")
endif()
execute_process(COMMAND ${VALIDATOR} ${OUTPUT} OUTPUT_VARIABLE validator_output
                ERROR_VARIABLE validator_output RESULT_VARIABLE validator_result)
if(NOT validator_result EQUAL 0)
  message(FATAL_ERROR "glslangValidator rejects ${SHADER} (flattened: ${OUTPUT}):\n"
                      "${validator_output}")
endif()
message(STATUS "${SHADER}: valid GLSL (${OUTPUT})")
