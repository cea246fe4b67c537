# One test executable per file format.
foreach(t atomic_file carmen_log g2o geotiff image_file map_server relations session_log tum)
  manifold_test(io_${t}_test SOURCES ${t}_test.cpp DEPS manifold::io manifold::test_support)
endforeach()
