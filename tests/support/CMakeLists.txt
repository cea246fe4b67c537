# Test support shared by the test folders: the one synthetic segment world and its laser, and
# scratch folders / file reads, shell commands, socket I/O. Linked as manifold::test_support.
add_library(manifold_test_support STATIC synthetic_world.cpp files.cpp command.cpp socket_io.cpp)
add_library(manifold::test_support ALIAS manifold_test_support)
target_include_directories(manifold_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(manifold_test_support PUBLIC manifold::scan manifold::geometry GTest::gtest)
