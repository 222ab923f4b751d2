# tracking tests: unit (fits, time base, calibration, detectors on rendered frames) and
# validation (synthetic H.264 clips with a known trajectory). Only with OpenCV.
if(WAVETANK_HAVE_TRACKING)
  wavetank_test(test_tracking_unit unit
    test_circle_fit.cpp test_timebase.cpp test_calibration.cpp test_detectors.cpp
    test_track_options.cpp test_synth_truth.cpp test_synth_effects.cpp test_gap_fill.cpp
    LIBS wavetank::tracking)
  wavetank_test(test_tracking_video validation
    test_video_accuracy.cpp test_video_robustness.cpp test_lens.cpp
    test_occlusion_status.cpp test_accuracy_goals.cpp test_phone_clips.cpp
    LIBS wavetank::tracking)
  wavetank_test(test_tracking_long long test_large_frames.cpp LIBS wavetank::tracking)
endif()
