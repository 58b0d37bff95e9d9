# Coverage maps (SPEC §9): OSMesa draws, libpng encodes, FreeType sets the text. All three stay
# inside src/; the public headers name none of their types.
find_package(OSMesa REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

sappo_add_library(render
  SOURCES src/maps.cpp src/top_view.cpp src/perspective_view.cpp src/views.cpp src/floor.cpp src/painter.cpp
          src/text.cpp src/palette.cpp src/png_encode.cpp src/osmesa_target.cpp
  PUBLIC_DEPS sappo::coverage
  PRIVATE_DEPS OSMesa::OSMesa PNG::PNG Freetype::Freetype nlohmann_json::nlohmann_json)

# find_dependency(OSMesa) in the installed package config needs the module beside it.
install(FILES ${PROJECT_SOURCE_DIR}/cmake/FindOSMesa.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sappo)
