# Finds every external dependency and fails configure with the Debian package to install.
# `tools/setup` installs exactly these packages.
include_guard(GLOBAL)
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: apt-get install pkg-config (or run tools/setup)")
endif()

# teleopsim_require_pkg(<target> <pkg-config module> <debian package>)
function(teleopsim_require_pkg target module package)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET GLOBAL ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR
      "teleopsim needs ${module} (pkg-config '${module}' not found): "
      "apt-get install ${package} (or run tools/setup)")
  endif()
  message(STATUS "teleopsim: ${module} ${${target}_VERSION}")
endfunction()

# teleopsim_require_cmake(<find_package name> <debian package>)
macro(teleopsim_require_cmake name package)
  find_package(${name} CONFIG QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "teleopsim needs ${name} (CMake package not found): "
      "apt-get install ${package} (or run tools/setup)")
  endif()
  message(STATUS "teleopsim: ${name} ${${name}_VERSION}")
endmacro()

# The six design-card dependencies.
teleopsim_require_cmake(Eigen3 libeigen3-dev)
# Debian ships float and double builds side by side; only the float64 one matches BT_USE_DOUBLE_PRECISION.
teleopsim_require_pkg(BULLET bullet-float64 libbullet-dev)
teleopsim_require_pkg(OSMESA osmesa libosmesa6-dev)
teleopsim_require_pkg(IPOPT ipopt coinor-libipopt-dev)
# control/nmpc.cpp replaces one routine of MUMPS 5.5, Ipopt's linear solver (its save-file
# sizing, nmpc.cpp says why), by its symbol: only when Ipopt's library needs exactly that MUMPS.
set(TELEOPSIM_MUMPS_5_5 OFF)
find_library(TELEOPSIM_DMUMPS_5_5 NAMES dmumps_seq-5.5)
find_library(TELEOPSIM_IPOPT_LIBRARY NAMES ipopt HINTS ${IPOPT_LIBRARY_DIRS})
if(TELEOPSIM_DMUMPS_5_5 AND TELEOPSIM_IPOPT_LIBRARY AND CMAKE_OBJDUMP)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${TELEOPSIM_IPOPT_LIBRARY}
                  OUTPUT_VARIABLE ipopt_headers ERROR_QUIET)
  if(ipopt_headers MATCHES "NEEDED +libdmumps_seq-5\\.5\\.so")
    set(TELEOPSIM_MUMPS_5_5 ON)
  endif()
endif()
message(STATUS "teleopsim: Ipopt links MUMPS 5.5 (its save-sizing stub): ${TELEOPSIM_MUMPS_5_5}")
teleopsim_require_pkg(IMGUI imgui libimgui-dev)
teleopsim_require_pkg(STB stb libstb-dev)

# Well-kept libraries used instead of hand-written code.
teleopsim_require_cmake(CLI11 libcli11-dev)
teleopsim_require_cmake(tomlplusplus libtomlplusplus-dev)
teleopsim_require_cmake(nlohmann_json nlohmann-json3-dev)
# SHA-256 of run directories and experiments (app/io/content_hash.cpp)
teleopsim_require_pkg(LIBCRYPTO libcrypto libssl-dev)
if(BUILD_TESTING)
  teleopsim_require_cmake(GTest libgtest-dev)
endif()
if(TELEOPSIM_BUILD_BENCHMARKS)
  teleopsim_require_cmake(benchmark libbenchmark-dev)
endif()

# The GUI (TELEOPSIM_BUILD_GUI): GLFW for the window and input, libGL for the context's GL.
if(TELEOPSIM_BUILD_GUI)
  teleopsim_require_pkg(GLFW glfw3 libglfw3-dev)
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL QUIET)
  if(NOT TARGET OpenGL::GL)
    message(FATAL_ERROR "teleopsim-gui needs libGL (OpenGL::GL not found): apt-get install libgl-dev "
                        "(or run tools/setup)")
  endif()
endif()
