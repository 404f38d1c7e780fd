# Packs SCENE with PACKER (and its OPTIONS) into OUT and fails unless OUT equals SEED byte for byte.
execute_process(COMMAND ${PACKER} ${SCENE} ${OUT} ${OPTIONS} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PACKER} ${SCENE} failed (${status})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${SEED} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${SEED} is not the packer's output for ${SCENE}: regenerate it "
                      "(tests/fuzz/CMakeLists.txt says how)")
endif()
