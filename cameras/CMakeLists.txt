# Camera models are part of occam_core (see core/CMakeLists.txt): a camera is one folder here, one
# GLSL file under shaders/cameras and one line in registry.cpp.
