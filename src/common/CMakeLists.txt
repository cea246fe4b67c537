manifold_module(common SOURCES ids.cpp result.cpp text.cpp DEPS)
