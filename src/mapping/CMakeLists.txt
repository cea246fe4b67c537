manifold_module(mapping SOURCES render.cpp map_image.cpp map_quality.cpp
                DEPS manifold::grid manifold::scan manifold::geometry ${OpenCV_LIBS})
