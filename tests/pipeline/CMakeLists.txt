# pipeline tests: the campaign reader's errors, time alignment, the buoy record readers, stage
# stamps, and an end-to-end run of a trimmed campaign on inputs written by the test (known
# offsets, amplitudes, reflection, decay period), with its report opened in headless Chromium.
wavetank_test(test_pipeline_units unit test_campaign.cpp test_align_records.cpp
  LIBS wavetank::pipeline wavetank::analysis wavetank::wavetheory)
if(ZLIB_FOUND)
  wavetank_test(test_pipeline_e2e unit test_end_to_end.cpp
    LIBS wavetank::pipeline wavetank::analysis wavetank::wavetheory nlohmann_json::nlohmann_json
         ZLIB::ZLIB)
endif()
