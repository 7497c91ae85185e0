# `cmake --install build [--prefix P]` puts aisketch in P/bin, its libtorch module in P/lib/aisketch, and what it reads at run time in
# P/share/aisketch/ (data/: robot profiles, configs, weights with their licences, fixtures; web/: the
# station's page), where the installed binary looks first. `cpack -G DEB` (run in build/) packages the
# same tree for /usr, with its Debian dependencies from dpkg-shlibdeps plus the 68-landmark model's
# package. The dlib landmark model itself stays in libdlib-data (/usr/share/dlib).
include(GNUInstallDirs)

install(TARGETS aisketch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The networks' module, where the installed binary looks for it (apps/pipeline/synthesis_module.hpp).
install(TARGETS aisketch_torch LIBRARY DESTINATION lib/aisketch)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aisketch/data
        PATTERN "station" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aisketch/web)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "aisketch")
set(CPACK_PACKAGE_VENDOR "AiSketch")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Face photo to line portrait, drawn time-optimally by a uArm Swift Pro")
set(CPACK_PACKAGE_CONTACT "AiSketch developers <aisketch@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libdlib-data")
set(CPACK_STRIP_FILES ON)
include(CPack)
