# The installed package, used by a project of its own out of tree.
add_test(NAME package_consumer_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DCCACHE=${MARSUPIAL_CCACHE} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package_consumer_test PROPERTIES LABELS long TIMEOUT 300)
