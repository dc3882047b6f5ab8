# Tests of the scripts (scripts/plot.py, sweep.sh, sweep.slurm, plot_sweep.py), run
# end to end with the formation-sim just built; Python under /usr/bin/python3 (Debian's h5py and
# matplotlib). Each makes and removes its own temporary folder.
set(scripts_test_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME scripts_plot
         COMMAND bash ${scripts_test_dir}/plot_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_plot_overlay
         COMMAND bash ${scripts_test_dir}/plot_overlay_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_plot_yaml
         COMMAND /usr/bin/python3 ${scripts_test_dir}/test_plot_yaml.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot.py)
add_test(NAME scripts_sweep
         COMMAND bash ${scripts_test_dir}/sweep_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME scripts_sweep_slurm
         COMMAND bash ${scripts_test_dir}/slurm_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
# Ctrl-C (SIGINT) and SIGTERM while points run, and while the sweep still checks them: exit 130,
# no child outlives the sweep, nothing left behind.
add_test(NAME scripts_sweep_interrupt
         COMMAND /usr/bin/python3 ${scripts_test_dir}/sweep_interrupt_test.py
                 $<TARGET_FILE:formation-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_plot scripts_plot_overlay scripts_plot_yaml scripts_sweep scripts_sweep_slurm
                     scripts_sweep_interrupt PROPERTIES LABELS scripts TIMEOUT 300)
# (each needs 10-20 s of CPU; 300 s of wall leaves room for a loaded 2-core machine)
# scripts/demo's Monte Carlo part: 3 x 200 paired runs and their figures (~26 s of CPU: ~15-25 s on 2
# idle cores, ~40 s when other work shares them).
add_test(NAME scripts_demo_monte_carlo
         COMMAND bash ${scripts_test_dir}/demo_test.sh $<TARGET_FILE:formation-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_demo_monte_carlo PROPERTIES LABELS "scripts;long" TIMEOUT 300)
