marsupial_test(eval_report_test SOURCES report_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_statistics_test SOURCES statistics_test.cpp DEPS marsupial::eval LABEL unit)
marsupial_test(eval_tether_shape_test SOURCES tether_shape_test.cpp DEPS marsupial::eval LABEL unit)
