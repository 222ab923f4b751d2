# analysis: series readers, wave statistics, spectra, reflection, decay, comparison, reports.
wavetank_module(analysis
  src/series.cpp
  src/table.cpp
  src/read_csv.cpp
  src/read_dualsphysics.cpp
  src/read_dat.cpp
  src/waves.cpp
  src/spectrum.cpp
  src/reflection_common.cpp
  src/reflection_arrays.cpp
  src/reflection_healy.cpp
  src/decay.cpp
  src/decay_release.cpp
  src/damped_sine_fit.cpp
  src/compare.cpp
  src/report.cpp
)
target_link_libraries(wavetank_analysis PUBLIC wavetank::wavetheory
                      PRIVATE fftw3::fftw3 Eigen3::Eigen fmt::fmt)
# gnuplot found by cmake/WavetankDependencies.cmake: default of ReportOptions::gnuplot.
if(GNUPLOT_EXECUTABLE)
  target_compile_definitions(wavetank_analysis PRIVATE WAVETANK_GNUPLOT_EXECUTABLE="${GNUPLOT_EXECUTABLE}")
endif()
