# A project of your own that uses an installed vmc: configure it with the prefix vmc was installed to.
#   cmake --install build --prefix $HOME/vmc-install            (in vmc's checkout)
#   cmake -S examples/cmake-consumer -B consumer-build -DCMAKE_PREFIX_PATH=$HOME/vmc-install
#   cmake --build consumer-build && consumer-build/one_leg_knee_bends
cmake_minimum_required(VERSION 3.18)
project(vmc_cmake_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(vmc 0.1 REQUIRED)

add_executable(one_leg_knee_bends one_leg_knee_bends.cpp)
target_link_libraries(one_leg_knee_bends PRIVATE vmc::simulation)
# The robot this example ships, used when no path is given on the command line.
target_compile_definitions(one_leg_knee_bends PRIVATE ONE_LEG_ROBOT_XML="${CMAKE_CURRENT_SOURCE_DIR}/robot.xml")
