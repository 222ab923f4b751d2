# tracking: video -> trajectory (readers and time base, detectors, calibration, synthetic clips).
# Built only when OpenCV is found (WAVETANK_HAVE_TRACKING); otherwise an empty INTERFACE target
# so that `target_link_libraries(... wavetank::tracking)` still resolves. Uses nothing of ours.
if(WAVETANK_HAVE_TRACKING)
  wavetank_module(tracking
    src/timebase.cpp
    src/video.cpp
    src/circle_fit.cpp
    src/outline.cpp
    src/colour.cpp
    src/template_match.cpp
    src/calibration.cpp
    src/calibration_io.cpp
    src/lens.cpp
    src/consistency.cpp
    src/gap_fill.cpp
    src/tracker.cpp
    src/trajectory_io.cpp
    src/figure.cpp
    src/synth.cpp
    src/synth_occluders.cpp
    src/synth_effects.cpp
    src/synth_encode.cpp)
  target_include_directories(wavetank_tracking SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(wavetank_tracking PUBLIC ${OpenCV_LIBS}
                        PRIVATE tomlplusplus::tomlplusplus)
else()
  add_library(wavetank_tracking INTERFACE)
  add_library(wavetank::tracking ALIAS wavetank_tracking)
endif()
