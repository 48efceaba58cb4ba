# config/: installed to <sysconfdir>/graspd (the daemon's configuration and the hand model it
# names) and <datadir>/graspd (the simulated world's scene and the example requests). The
# installed graspd.yaml keeps its records where the service keeps its state.
include(GNUInstallDirs)
file(READ graspd.yaml graspd_yaml)
string(REPLACE "record_directory: ../build/records" "record_directory: /var/lib/graspd" graspd_yaml "${graspd_yaml}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/graspd.yaml "${graspd_yaml}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS graspd.yaml)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspd.yaml DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/graspd)
install(DIRECTORY hands DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/graspd)
install(FILES mock_world.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/graspd)
install(DIRECTORY hands scenarios grasps forces DESTINATION ${CMAKE_INSTALL_DATADIR}/graspd)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
