# libpasim_vpp: the static VPP (thesis eq. 3.1 and figure 3.9): equilibrium of a boat
# for a true wind, trim optimisation and polars, on top of the host's equations of
# motion. KINSOL (SUNDIALS 6.4) solves the equilibria.
find_package(SUNDIALS 6 REQUIRED COMPONENTS kinsol nvecserial sunmatrixdense sunlinsoldense)
# NLopt (Debian libnlopt-cxx-dev): the trim optimiser's bound-constrained BOBYQA.
# Cairo (Debian libcairo2-dev): the polar plot, drawn once for both SVG and PNG.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
add_library(pasim_vpp STATIC src/nonlinear_solver.cpp src/equilibrium.cpp src/polar.cpp src/trim_optimiser.cpp src/seed.cpp src/linearise.cpp src/lqr.cpp)
target_include_directories(pasim_vpp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pasim_vpp
  PUBLIC pasim_host Eigen3::Eigen
  PRIVATE fmt::fmt PkgConfig::CAIRO NLopt::nlopt_cxx SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense pasim_warnings)
