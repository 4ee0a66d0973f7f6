# Tests of siftvs::experiments: one executable per source file of src/experiments.
set(_experiments_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sim/lsan.supp")
siftvs_add_gtest(test_csv_log SOURCES test_csv_log.cpp LIBS siftvs::experiments)
siftvs_add_gtest(test_run_summary SOURCES test_run_summary.cpp LIBS siftvs::experiments)
siftvs_add_gtest(test_rendered_observer SOURCES test_rendered_observer.cpp LIBS siftvs::experiments
  PROPERTIES LABELS sim ENVIRONMENT "${_experiments_env}")
siftvs_add_gtest(test_simulated_servo SOURCES test_simulated_servo.cpp LIBS siftvs::experiments siftvs_perception_internal
  PROPERTIES LABELS closed_loop ENVIRONMENT "${_experiments_env}")
siftvs_add_gtest(test_ideal_observer SOURCES test_ideal_observer.cpp LIBS siftvs::experiments
  PROPERTIES LABELS sim ENVIRONMENT "${_experiments_env}")
siftvs_add_gtest(test_perturbations SOURCES test_perturbations.cpp LIBS siftvs::experiments)
siftvs_add_gtest(test_texture_perturbation SOURCES test_texture_perturbation.cpp LIBS siftvs::experiments)
siftvs_add_gtest(test_key_views SOURCES test_key_views.cpp LIBS siftvs::experiments
  PROPERTIES LABELS closed_loop ENVIRONMENT "${_experiments_env}")
