# config/: installed to <sysconfdir>/graspd (the real hardware's configuration, graspd.yaml, and
# the hand model it names) and <datadir>/graspd (the simulated world's two files in sim/, the hand
# models they name and the example requests). The hardware file keeps its records where the
# service keeps its state (/var/lib/graspd).
include(GNUInstallDirs)
install(FILES graspd.yaml DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/graspd)
install(DIRECTORY hands DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/graspd)
install(DIRECTORY sim DESTINATION ${CMAKE_INSTALL_DATADIR}/graspd)
install(DIRECTORY hands scenarios grasps forces DESTINATION ${CMAKE_INSTALL_DATADIR}/graspd)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
