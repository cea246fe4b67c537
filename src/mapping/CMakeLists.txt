# mapping: graph scans -> occupancy grid -> annotated image; returns images, never writes files.
manifold_module(mapping SOURCES render.cpp map_image.cpp
                DEPS manifold::grid manifold::scan manifold::geometry ${OpenCV_LIBS})
