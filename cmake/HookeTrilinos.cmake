# Finds Trilinos 13.2 (Debian's packages by default; any other install through Trilinos_DIR or
# CMAKE_PREFIX_PATH) and exposes it as one interface target, hooke_trilinos. Installed with
# Hooke, so that find_package(Hooke) finds the same Trilinos the same way.
#
# Two things in Trilinos 13.2's exported configuration need mending (measured on Debian 12):
#  * its imported targets carry no include directories, no MPI and no OpenMP flags, so we add them;
#  * Debian's Tacho target names scotch .so symlinks (and a scotch include folder) that
#    trilinos-all-dev does not install, which breaks the link. scripts/install-deps.sh installs
#    them (libptscotch-dev, for Zoltan2's Scotch header); for a Trilinos without them, absolute
#    paths that do not exist are dropped.

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Trilinos 13.2 REQUIRED
  COMPONENTS Teuchos Kokkos KokkosKernels TpetraCore Belos Ifpack2 Amesos2 NOX Thyra Zoltan2Core
             ThyraTpetraAdapters Stratimikos MueLu)

# Distribution/Partition = Graph calls Zoltan2's Scotch, which Debian's build has; a Trilinos
# built without it would fail at compile time, far from the cause.
if(NOT "Scotch" IN_LIST Zoltan2Core_TPL_LIST)
  message(FATAL_ERROR "Hooke: the Trilinos at ${Trilinos_DIR} has Zoltan2 without Scotch; "
    "configure it with -DTPL_ENABLE_Scotch=ON (scripts/build-trilinos-openmp.sh does)")
endif()

function(_hooke_drop_missing_paths out_var)
  set(kept)
  foreach(lib IN LISTS ARGN)
    if(IS_ABSOLUTE "${lib}" AND NOT EXISTS "${lib}")
      continue()
    endif()
    list(APPEND kept "${lib}")
  endforeach()
  set(${out_var} "${kept}" PARENT_SCOPE)
endfunction()

foreach(target IN LISTS Trilinos_LIBRARIES)
  if(TARGET ${target})
    get_target_property(deps ${target} INTERFACE_LINK_LIBRARIES)
    if(deps)
      _hooke_drop_missing_paths(deps ${deps})
      set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${deps}")
    endif()
  endif()
endforeach()
_hooke_drop_missing_paths(Trilinos_TPL_LIBRARIES ${Trilinos_TPL_LIBRARIES})
# Debian's list also names /usr/include/scotch, absent without libscotch-dev; CMake refuses
# imported targets (find_package(Hooke)) whose include directories do not exist.
_hooke_drop_missing_paths(Trilinos_TPL_INCLUDE_DIRS ${Trilinos_TPL_INCLUDE_DIRS})

if(TARGET hooke_trilinos)
  return()
endif()
add_library(hooke_trilinos INTERFACE)
target_include_directories(hooke_trilinos SYSTEM INTERFACE
  ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(hooke_trilinos INTERFACE
  ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
# An OpenMP build of Trilinos reports -fopenmp here; Debian's Serial build reports nothing.
if(Trilinos_CXX_COMPILER_FLAGS)
  separate_arguments(_hooke_trilinos_flags UNIX_COMMAND "${Trilinos_CXX_COMPILER_FLAGS}")
  list(FILTER _hooke_trilinos_flags INCLUDE REGEX "^-f?openmp|^-pthread")
  target_compile_options(hooke_trilinos INTERFACE ${_hooke_trilinos_flags})
  target_link_options(hooke_trilinos INTERFACE ${_hooke_trilinos_flags})
endif()

message(STATUS "Hooke: Trilinos ${Trilinos_VERSION} from ${Trilinos_DIR}")
