# graspd::service and graspd: the process — the threads wired together, the drivers through
# their lifecycle, sd_notify's protocol (libsystemd for the watchdog's interval), signals; graspd's main().
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(graspd_service STATIC
  src/device_set.cpp
  src/goal_intake.cpp
  src/goal_intake_thread.cpp
  src/grasp_service.cpp
  src/grasp_state_file.cpp
  src/ip_address_allow.cpp
  src/record_writer.cpp
  src/service_health.cpp
  src/service_settings.cpp
  src/signal_watcher.cpp
  src/supervisor_step.cpp
  src/systemd_notifier.cpp
)
add_library(graspd::service ALIAS graspd_service)
target_include_directories(graspd_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_service
  PUBLIC graspd::sequencer graspd::worker graspd::control graspd::records graspd::logging graspd::driver_loader
  PRIVATE PkgConfig::SYSTEMD)

add_executable(graspd src/graspd_main.cpp)
target_link_libraries(graspd PRIVATE graspd_service graspd_dds)
install(TARGETS graspd RUNTIME DESTINATION bin)
# graspd loads its drivers at run time: building graspd builds the plugins it names by default.
add_dependencies(graspd graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)
