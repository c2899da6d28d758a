add_executable(zbuf main.cpp)
