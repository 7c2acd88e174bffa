seakeep_add_test(test_common
  SOURCES test_conventions.cpp test_environment.cpp test_motion.cpp test_results.cpp
          test_case_table.cpp test_csv.cpp test_spectra.cpp test_quadrature.cpp test_special_functions.cpp test_struve.cpp test_interpolation.cpp
  LIBS seakeep::common)
