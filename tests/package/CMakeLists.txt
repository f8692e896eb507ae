# The Debian packages (cmake/GazelightPackaging.cmake): cpack into a scratch folder, then each
# package's files and Depends checked (check_packages.sh). Needs dpkg-dev (dpkg-shlibdeps), which
# build-essential brings; installing them in Debian roots is tools/test-packages.sh.
if(GAZELIGHT_DEB_ARCH AND NOT GAZELIGHT_SANITIZE)
  add_test(NAME package.deb_contents
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_packages.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/test-output/packages ${GAZELIGHT_DEB_ARCH} ${CMAKE_LIBRARY_ARCHITECTURE}
                   ${PROJECT_VERSION} $<TARGET_EXISTS:gazelight-bench-mesa> $<TARGET_EXISTS:gazelight_display_sdl>)
  set_tests_properties(package.deb_contents PROPERTIES LABELS "package;install" TIMEOUT 300)
endif()
