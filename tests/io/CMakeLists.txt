# Tests of the hanimkit-io plugin: format core units (cmocka) and the CLI end to end.
if(TARGET hk_io_core)
  find_package(ZLIB REQUIRED)
  hk_add_test(test_io_ply SHARED SOURCES test_io_ply.c LIBRARIES hk_io_core ZLIB::ZLIB TIMEOUT 120
              LABELS io)
  hk_add_test(test_io_obj SHARED SOURCES test_io_obj.c LIBRARIES hk_io_core TIMEOUT 120 LABELS io)
  hk_add_test(test_io_lnd SHARED SOURCES test_io_lnd.c LIBRARIES hk_io_core TIMEOUT 120 LABELS io)
  if(TARGET hanimkit)
    hk_add_test(test_io_cli SHARED SOURCES test_io_cli.c LIBRARIES hk_io_core ZLIB::ZLIB
                DEPENDS hanimkit hanimkit-io TIMEOUT 300 LABELS io)
  endif()
endif()
