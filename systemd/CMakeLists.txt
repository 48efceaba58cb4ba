# systemd/: graspd's unit and its companions. The unit names graspd's absolute paths, so it is
# written at install time for the prefix actually installed to (`cmake --install --prefix`).
include(GNUInstallDirs)
install(CODE "
  set(prefix \"\${CMAKE_INSTALL_PREFIX}\")
  if(prefix STREQUAL \"/usr\")
    set(GRASPD_CONFIG_DIR /etc/graspd)
  else()
    set(GRASPD_CONFIG_DIR \"\${prefix}/${CMAKE_INSTALL_SYSCONFDIR}/graspd\")
  endif()
  set(GRASPD_BIN_DIR \"\${prefix}/${CMAKE_INSTALL_BINDIR}\")
  set(GRASPD_DOC_DIR \"\${prefix}/${CMAKE_INSTALL_DOCDIR}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/graspd.service.in\"
                 \"\$ENV{DESTDIR}\${prefix}/lib/systemd/system/graspd.service\" @ONLY)
  message(STATUS \"Installing: \$ENV{DESTDIR}\${prefix}/lib/systemd/system/graspd.service\")
")
install(FILES graspd.sysusers DESTINATION lib/sysusers.d RENAME graspd.conf)
