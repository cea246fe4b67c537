# io: file formats only (session log, CARMEN log, g2o, TUM, relations, map_server, images,
# GeoTIFF + world files, atomic writes). Configuration is the config module's.
manifold_module(io
  SOURCES atomic_file.cpp carmen_log.cpp g2o.cpp geotiff.cpp image_file.cpp landmarks_csv.cpp
          line_reader.cpp map_server.cpp
          relations.cpp session_log.cpp tum.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::grid manifold::graph
       yaml-cpp ZLIB::ZLIB ${OpenCV_LIBS} GeoTIFF::GeoTIFF TIFF::TIFF)
