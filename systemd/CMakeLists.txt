# systemd/: graspd's unit and its companions, installed with the paths of the install prefix.
include(GNUInstallDirs)
set(GRASPD_BIN_DIR ${CMAKE_INSTALL_FULL_BINDIR})
set(GRASPD_CONFIG_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/graspd)
set(GRASPD_DOC_DIR ${CMAKE_INSTALL_FULL_DOCDIR})
configure_file(graspd.service.in ${CMAKE_CURRENT_BINARY_DIR}/graspd.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspd.service DESTINATION lib/systemd/system)
install(FILES graspd.sysusers DESTINATION lib/sysusers.d RENAME graspd.conf)
