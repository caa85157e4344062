marsupial_test(eval_report_test SOURCES report_test.cpp DEPS marsupial::eval LABEL unit)
