qs_add_test(test_scene SOURCES test_flow_scene.cpp LIBS qs_scene)
