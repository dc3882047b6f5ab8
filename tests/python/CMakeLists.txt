# The formation_sim Python reader (python/formation_sim, docs/python.md) with Debian's
# python3-pytest, on result files the executable just built writes; and the example script
# examples/python/explore_result.py run end to end. The reader's tests take 30-60 s on a loaded
# 2-core machine (the malformed Monte Carlo files each go through plot.py twice).
add_test(NAME python_reader
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_example
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/python/explore_result.py
                 --plot ${CMAKE_CURRENT_BINARY_DIR}/example_figures)
set_tests_properties(python_reader python_example PROPERTIES
    LABELS python TIMEOUT 300
    ENVIRONMENT "FORMATION_SIM=$<TARGET_FILE:formation-sim>;PYTHONDONTWRITEBYTECODE=1")
# The package installed with pip into a venv in a temporary folder, offline, and used from
# another folder (import, metadata, python -m formation_sim.plot, formation-sim-plot).
add_test(NAME python_pip_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_test.sh
                 $<TARGET_FILE:formation-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(python_pip_install PROPERTIES LABELS python TIMEOUT 300)
