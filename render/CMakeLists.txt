# Coverage maps (SPEC §9): OSMesa draws, libpng encodes, FreeType sets the text. All three stay
# inside src/; the public headers name none of their types.
find_package(OSMesa REQUIRED)  # headers at build time; the library is opened at run time
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

sappo_add_library(render
  SOURCES src/maps.cpp src/top_view.cpp src/perspective_view.cpp src/views.cpp src/floor.cpp
          src/painter.cpp src/text.cpp src/palette.cpp src/png_encode.cpp src/osmesa_target.cpp
          src/verify_maps.cpp src/track_map.cpp src/error_cdf.cpp src/label_layout.cpp src/house_curve.cpp src/plot.cpp
  PUBLIC_DEPS sappo::coverage
  PRIVATE_DEPS PNG::PNG Freetype::Freetype nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Not OSMesa::OSMesa: linking libOSMesa would load Mesa and LLVM into every `sappo` command.
target_include_directories(sappo_render PRIVATE ${OSMesa_INCLUDE_DIR})
