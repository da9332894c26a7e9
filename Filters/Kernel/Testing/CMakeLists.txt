add_executable(txkKernelTests
  TestPlaneMapping.cpp)
target_link_libraries(txkKernelTests PRIVATE Texkit::Kernel GTest::gtest GTest::gtest_main)
# One ctest entry per GoogleTest case, labelled 'unit'.
gtest_discover_tests(txkKernelTests
  TEST_PREFIX "kernel."
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)
