# Whole scenes through the command line.
# The quick-condition scenes' physics checks (small-30, fcc-30, paper-200) are validation cases
# (validation/quick_condition_*), which make test runs once, in validate-quick.
add_subdirectory(stability)
# Issue 17: the DEM and the LBM forces give the same bits with 1 and 2 threads.
add_test(NAME determinism_threads COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_threads.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/determinism)
qs_test_timeout(determinism_threads 900)
# Issue 17: warnings and nulls where a quick condition's numbers would mislead (no onset in the
# ramp, channels open to the floor, lattice porosity off the geometric one), none on a random packing.
add_test(NAME quick_condition_warnings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/warnings/check_warnings.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/warnings)
qs_test_timeout(quick_condition_warnings 600)
# Issue 17: SIGINT/SIGTERM leave a result.json marked incomplete and exit 130/143.
add_test(NAME interrupt_partial_result COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interrupt/check_interrupt.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
qs_test_timeout(interrupt_partial_result 300)
# Issue 17: SIGTERM in the LBM reference solve, then --resume: the same result.json figures.
add_test(NAME interrupt_resume COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interrupt/check_resume.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/resume)
qs_test_timeout(interrupt_resume 600)
# Issue 18: the key reference is current, and every template runs as it is.
add_test(NAME scene_reference_current COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/keys/check_reference.py
         $<TARGET_FILE:quicksand> ${PROJECT_SOURCE_DIR})
add_test(NAME scene_templates_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/keys/check_templates.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/templates)
qs_test_timeout(scene_templates_run 600)
# Issue 18: provenance in result.json, scene.resolved.toml reproduces the run, folders that cannot mix runs.
add_test(NAME run_folder_provenance COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/outputs/check_outputs.py
         $<TARGET_FILE:quicksand> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/outputs)
qs_test_timeout(run_folder_provenance 600)
# Issue 18: the ParaView files (fields.vti, grains.vtp, ramp.pvd) read back with VTK's readers
# agree with result.json and the CSV files (installs python3-vtk9 if missing).
add_test(NAME paraview_files COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_paraview.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/paraview)
qs_test_timeout(paraview_files 600)
# Issue 18: --log-json, one JSON object a line per progress event, from every stage.
add_test(NAME progress_log_json COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/progress/check_log_json.py
         $<TARGET_FILE:quicksand> ${CMAKE_CURRENT_BINARY_DIR}/progress)
qs_test_timeout(progress_log_json 300)
# Issue 14: float storage against double on a quick condition, within the stop rule's tolerance.
add_test(NAME precision_float_vs_double
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/precision/check_float.py $<TARGET_FILE:quicksand>)
qs_test_timeout(precision_float_vs_double 300)
