# daemon/: graspd and the libraries it is built from, one folder per responsibility:
#   config/     reading documents and graspd's configuration (graspd::config)
#   logging/    the spdlog drain of the loop's RT-safe log queue (graspd::logging)
#   control/    the control loop — real-time: planner_online, rt and the driver interface only
#   worker/     the worker thread: the offline planner and the online force problem
#   sequencer/  the grasp procedure as a plain state machine
#   records/    the flight recorder dump and the grasp records, written atomically
#   service/    the process: threads, drivers, sd_notify, signals; graspd's main()
#   dds/        the public DDS interface: graspd.idl and its generated types (graspd::dds_types)
add_subdirectory(config)
add_subdirectory(logging)
add_subdirectory(control)
add_subdirectory(worker)
add_subdirectory(sequencer)
add_subdirectory(records)
add_subdirectory(service)
add_subdirectory(dds)
