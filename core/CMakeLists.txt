# The core mesher: CGAL + Eigen, never VTK.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED) # the restricted Delaunay update's parallel loops

# CGAL-heavy code lives in few translation units (each takes about a minute at -O2).
file(GLOB ISOTET_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB ISOTET_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/isotet/*.h)

add_library(IsoTetCore ${ISOTET_CORE_SOURCES} ${ISOTET_CORE_HEADERS})
add_library(IsoTet::Core ALIAS IsoTetCore)
target_include_directories(IsoTetCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(IsoTetCore PRIVATE CGAL::CGAL Eigen3::Eigen TBB::tbb)
set_target_properties(IsoTetCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(IsoTetCore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# Exported as IsoTet::Core, the name the build tree uses (alias above).
set_target_properties(IsoTetCore PROPERTIES EXPORT_NAME Core)
install(TARGETS IsoTetCore EXPORT IsoTetTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/isotet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
