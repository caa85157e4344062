marsupial_test(catenary_solver_test SOURCES solver_test.cpp DEPS marsupial::catenary LABEL unit)
