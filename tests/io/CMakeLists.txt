# One test executable per file format.
foreach(t atomic_file carmen_log carmen_profile g2o geo_raster geotiff geojson image_file image_header
          landmarks_csv map_server mission_folder mission_report relations session_log tum)
  manifold_test(io_${t}_test SOURCES ${t}_test.cpp DEPS manifold::io manifold::test_support)
endforeach()
