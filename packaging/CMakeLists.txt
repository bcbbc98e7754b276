# What `cmake --install` and `cpack -G DEB` put where (FHS paths under CMAKE_INSTALL_PREFIX,
# /usr in the .deb), the generated manual page, and the tests of the package (packaging/README.md).
include(GNUInstallDirs)
set(DIVENAV_RESOURCES ${PROJECT_SOURCE_DIR}/resources)
set(DIVENAV_APP_ID org.divenav.DiveNav)

install(FILES ${DIVENAV_RESOURCES}/${DIVENAV_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${DIVENAV_RESOURCES}/${DIVENAV_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# Dive-log MIME types freedesktop's database lacks; shared-mime-info's dpkg trigger picks it up.
install(FILES ${DIVENAV_RESOURCES}/divenav-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${DIVENAV_APP_ID}.xml)
install(DIRECTORY ${DIVENAV_RESOURCES}/icons/hicolor DESTINATION ${CMAKE_INSTALL_DATADIR}/icons)
# Data the program reads at run time: core/CMakeLists.txt installs resources/magnetic (the World
# Magnetic Model) to ${CMAKE_INSTALL_DATADIR}/divenav/magnetic and resources/modes (the learned mode
# classifier's forest) to .../divenav/modes; install_test.sh checks both are packaged.

# The manual page, generated from the commands' own help at every build of divenav.
set(DIVENAV_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/divenav.1)
add_custom_command(
  OUTPUT ${DIVENAV_MAN_PAGE} ${DIVENAV_MAN_PAGE}.gz
  COMMAND ${CMAKE_COMMAND} -DDIVENAV=$<TARGET_FILE:divenav> -DOUT=${DIVENAV_MAN_PAGE}
          -DOUT_GZ=${DIVENAV_MAN_PAGE}.gz -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
  DEPENDS divenav ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
  COMMENT "Writing the manual page divenav.1 from `divenav help --all`"
  VERBATIM)
add_custom_target(divenav_man_page ALL DEPENDS ${DIVENAV_MAN_PAGE})
install(FILES ${DIVENAV_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(DIVENAV_BUILD_TESTS)
  # Validators from Debian's desktop-file-utils and appstream (packaging/build-depends.txt).
  find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
  find_program(APPSTREAMCLI appstreamcli)
  find_program(UPDATE_MIME_DATABASE update-mime-database)
  if(NOT DESKTOP_FILE_VALIDATE OR NOT APPSTREAMCLI)
    message(SEND_ERROR "desktop-file-validate and appstreamcli are needed for the tests: "
                       "apt-get install desktop-file-utils appstream (packaging/build-depends.txt)")
  endif()
  add_test(NAME desktop-file-validate
           COMMAND ${DESKTOP_FILE_VALIDATE} ${DIVENAV_RESOURCES}/${DIVENAV_APP_ID}.desktop)
  # desktop-file-validate prints hints yet exits 0: a hint is a defect too.
  set_tests_properties(desktop-file-validate PROPERTIES FAIL_REGULAR_EXPRESSION "error|warning|hint")
  add_test(NAME appstream-validate
           COMMAND ${APPSTREAMCLI} validate --no-net --explain
                   ${DIVENAV_RESOURCES}/${DIVENAV_APP_ID}.metainfo.xml)
  # groff's warnings (bad escapes, unknown macros) would show as garbage in the rendered page.
  find_program(MAN_PROGRAM man)
  if(MAN_PROGRAM)
    add_test(NAME man-page-renders
             COMMAND sh -c "MANWIDTH=80 '${MAN_PROGRAM}' --warnings -l '${DIVENAV_MAN_PAGE}' 2>&1 >/dev/null | grep . && exit 1; exit 0")
  endif()
  add_test(NAME mime-xml-valid
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mime_test.sh ${DIVENAV_RESOURCES}/divenav-mime.xml
                   ${CMAKE_CURRENT_BINARY_DIR}/mime-test)
  # Builds the .deb with cpack, unpacks it into a temporary root and runs divenav from there.
  add_test(NAME package-installs-and-runs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install-test ${PROJECT_VERSION})
  set_tests_properties(package-installs-and-runs PROPERTIES TIMEOUT 600 RESOURCE_LOCK cpack)
endif()
