# mapping: graph scans -> occupancy grid -> annotated image, and the judges' layers (jury layer,
# cleared area, annotated map); returns images, never writes files.
manifold_module(mapping SOURCES render.cpp map_image.cpp raster_frame.cpp cleared_area.cpp
                jury_layer.cpp annotated_map.cpp label_placement.cpp map_legend.cpp report_input.cpp victim_merge.cpp
                DEPS manifold::grid manifold::scan manifold::geometry ${OpenCV_LIBS})
