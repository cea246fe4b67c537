# io: file formats only (session log, CARMEN log, g2o, TUM, relations, map_server, images,
# GeoTIFF + world files, atomic writes) and the judges' report formats (GeoJSON, CSV, victims.txt,
# report.yaml); the station composes them into the report bundle (station/report_export.h).
# Configuration is the config module's.
manifold_module(io
  SOURCES atomic_file.cpp carmen_log.cpp carmen_profile.cpp flat_yaml.cpp g2o.cpp geo_raster.cpp
          geotiff.cpp image_file.cpp image_header.cpp landmarks_csv.cpp line_reader.cpp
          map_server.cpp relations.cpp session_log.cpp tum.cpp mission_report.cpp geojson.cpp
          mission_folder.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::grid manifold::graph
       manifold::mapping
       yaml-cpp ZLIB::ZLIB ${OpenCV_LIBS} GeoTIFF::GeoTIFF TIFF::TIFF)
