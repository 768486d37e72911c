qs_add_test(test_lbm SOURCES test_poiseuille.cpp test_conservation.cpp test_mrt.cpp test_regularized.cpp LIBS qs_lbm)
