# The sweep floor: many runs of one world with keys varied, on every core and
# across the ranks of an MPI job (docs/sweeps.md). Above the API: it uses the
# public headers <sixmat/...> only and links libsixmat.
file(GLOB SIXMAT_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sixmat_sweep STATIC ${SIXMAT_SWEEP_SOURCES})
target_include_directories(sixmat_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sixmat_sweep PUBLIC sixmat::sixmat sixmat_support PRIVATE tomlplusplus::tomlplusplus Threads::Threads)
# OpenMPI where it is installed (Debian: openmpi-bin, libopenmpi-dev); without
# it a sweep runs in one process and refuses to run under mpirun.
option(SIXMAT_WITH_MPI "Sweeps across the ranks of an MPI job, where MPI is found" ON)
if(SIXMAT_WITH_MPI)
  # FindMPI tries its C component with a C compiler; the sources stay C++.
  include(CheckLanguage)
  check_language(C)
  if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI COMPONENTS C)
  endif()
endif()
if(SIXMAT_WITH_MPI AND MPI_C_FOUND)
  target_link_libraries(sixmat_sweep PRIVATE MPI::MPI_C)
  target_compile_definitions(sixmat_sweep PUBLIC SIXMAT_HAVE_MPI=1
    PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)  # the C API only, from C++
  set(SIXMAT_HAVE_MPI ON PARENT_SCOPE)
  set(SIXMAT_MPIEXEC ${MPIEXEC_EXECUTABLE} PARENT_SCOPE)
else()
  target_compile_definitions(sixmat_sweep PUBLIC SIXMAT_HAVE_MPI=0)
  set(SIXMAT_HAVE_MPI OFF PARENT_SCOPE)
  message(STATUS "MPI not found: sixmat sweep runs in one process only")
endif()
