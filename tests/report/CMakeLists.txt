# The main job's work (toolchain/ch5-lwr.sh: collision-free runs, the fit, the scored run
# and its page) as a user runs it, and what it must show:
# - the page opened in a real browser (Debian's Chromium): every image loads, the results
#   table has a row per family of the run's summary, links resolve; a screenshot is saved;
# - every plot title and legend drawn as written (rendered as SVG by gnuplot);
# - the fit equals the shipped host_sim/scenes/calibrations/ch5-lwr.yaml (the scene applies it
#   by itself), and the time-variant family and the decision raise no false alarm.
set(main_job_out ${CMAKE_CURRENT_BINARY_DIR}/ch5-lwr)
add_test(NAME ch5_lwr_main_job
         COMMAND ${CMAKE_COMMAND} -E env BUILD_DIR=${PROJECT_BINARY_DIR} STAGE_FROM=1
                 bash toolchain/ch5-lwr.sh ${main_job_out}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(ch5_lwr_main_job PROPERTIES FIXTURES_SETUP ch5_lwr_results
                     PASS_REGULAR_EXPRESSION "Report: ${main_job_out}/index.html")

add_test(NAME ch5_lwr_report_in_browser
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${main_job_out}/index.html
                 --summary ${main_job_out}/ch5-lwr_summary.csv --screenshot ${CMAKE_CURRENT_BINARY_DIR}/ch5-lwr-report.png)
add_test(NAME ch5_lwr_plot_titles_as_written
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_titles.py ${main_job_out}/ch5-lwr_plots.gp)
add_test(NAME ch5_lwr_calibration_up_to_date
         COMMAND ${CMAKE_COMMAND} -E compare_files ${main_job_out}/fit/ch5-lwr-calibration.yaml
                 ${PROJECT_SOURCE_DIR}/host_sim/scenes/calibrations/ch5-lwr.yaml)
# The summary's columns: family,collisions,detected,missed,false_alarms,...
add_test(NAME ch5_lwr_time_variant_no_false_alarm
         COMMAND awk -F, "($1 == \"time_variant\" || $1 == \"decision\") && $5 == 0 { n++ } END { exit n != 2 }"
                 ${main_job_out}/ch5-lwr_summary.csv)
set_tests_properties(ch5_lwr_report_in_browser ch5_lwr_plot_titles_as_written ch5_lwr_calibration_up_to_date
                     ch5_lwr_time_variant_no_false_alarm PROPERTIES FIXTURES_REQUIRED ch5_lwr_results)
# The checks can fail: a page with an image missing and a table row renamed is refused.
add_test(NAME ch5_lwr_report_check_refuses_a_broken_page
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/broken_page_test.sh ${TAUGUARD_DEBIAN_PYTHON3}
                 ${CMAKE_CURRENT_SOURCE_DIR} ${main_job_out} ${CMAKE_CURRENT_BINARY_DIR}/broken)
set_tests_properties(ch5_lwr_report_check_refuses_a_broken_page PROPERTIES FIXTURES_REQUIRED ch5_lwr_results
                     PASS_REGULAR_EXPRESSION "refused as it should be")
