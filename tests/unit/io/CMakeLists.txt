qs_add_test(test_io SOURCES test_io.cpp LIBS qs_io)
