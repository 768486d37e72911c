qs_add_test(test_scene SOURCES test_flow_scene.cpp test_quick_scene.cpp test_keys.cpp LIBS qs_scene)
