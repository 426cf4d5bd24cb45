

# `ballast shapes`: exit code 2 and a message naming the option for bad parameters, reproducible output.
add_test(NAME apps_shapes_cli
         COMMAND ${CMAKE_COMMAND} -DBALLAST=$<TARGET_FILE:ballast> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shapes_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/test_shapes_cli.cmake)
