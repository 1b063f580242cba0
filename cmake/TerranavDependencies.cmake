# Finds every external dependency once and exposes each as an imported target.
# Shared with the installed package config (terranavConfig.cmake includes this file).
include(CMakeFindDependencyMacro)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)        # target: yaml-cpp (0.7 has no namespace)
find_package(tinyxml2 REQUIRED)        # target: tinyxml2::tinyxml2
find_package(PNG REQUIRED)             # target: PNG::PNG
find_package(GDAL CONFIG REQUIRED)     # target: GDAL::GDAL (libgdal-dev 3.6)
find_package(fcl REQUIRED)             # target: fcl
find_package(PkgConfig REQUIRED)
pkg_check_modules(TERRANAV_CAIRO REQUIRED IMPORTED_TARGET cairo)
# Bullet through pkg-config: Debian's BulletConfig.cmake carries relative paths. Float build.
pkg_check_modules(TERRANAV_BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)         # target: SQLite::SQLite3 (libsqlite3-dev; study databases)

# OMPL 1.5.2 exports variables only: wrap them once in an imported target.
find_package(ompl REQUIRED)
if(NOT TARGET terranav_ext::ompl)
  add_library(terranav_ext::ompl INTERFACE IMPORTED)
  set_target_properties(terranav_ext::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
