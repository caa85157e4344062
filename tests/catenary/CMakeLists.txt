marsupial_test(catenary_solver_test SOURCES solver_test.cpp DEPS marsupial::catenary LABEL unit)
marsupial_test(catenary_curve_test SOURCES curve_test.cpp DEPS marsupial::catenary LABEL unit)
marsupial_test(catenary_distance_test SOURCES distance_test.cpp DEPS marsupial::catenary LABEL unit)
marsupial_test(catenary_autodiff_test SOURCES catenary_autodiff_test.cpp DEPS marsupial::catenary LABEL unit)
