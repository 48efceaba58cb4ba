# Tests of graspctl: its commands as library calls, and the real binary end to end.
graspd_test(test_graspctl test_graspctl_analyze.cpp test_graspctl_forces.cpp test_graspctl_plan.cpp)
target_link_libraries(test_graspctl PRIVATE graspctl_commands)

# The real binary, end to end: the demo grasp analyses, a bad document fails with a clear line.
add_test(NAME "graspctl: analyze the seed cylinder grasp"
         COMMAND graspctl analyze ${PROJECT_SOURCE_DIR}/config/grasps/seed_cylinder_five_finger.json)
set_tests_properties("graspctl: analyze the seed cylinder grasp" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"force_closure\": true")
add_test(NAME "graspctl: analyze rejects a bad friction with a named field"
         COMMAND sh -c "echo '{\"contacts\": [], \"friction\": -1}' | $<TARGET_FILE:graspctl> analyze - ; test $? -eq 1")
set_tests_properties("graspctl: analyze rejects a bad friction with a named field" PROPERTIES
                     PASS_REGULAR_EXPRESSION "graspctl analyze: contacts")

add_test(NAME "graspctl: plan the seed cylinder task"
         COMMAND graspctl plan ${PROJECT_SOURCE_DIR}/config/scenarios/seed_cylinder_task.yaml)
set_tests_properties("graspctl: plan the seed cylinder task" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"feasible\": true")
add_test(NAME "graspctl: plan rejects a negative radius with a named field"
         COMMAND sh -c "sed -e 's/radius: 0.0225/radius: -1/' -e 's#[.][.]/hands/#${PROJECT_SOURCE_DIR}/config/hands/#' ${PROJECT_SOURCE_DIR}/config/scenarios/seed_cylinder.yaml > plan_bad_radius.yaml && $<TARGET_FILE:graspctl> plan plan_bad_radius.yaml; test $? -eq 1")
set_tests_properties("graspctl: plan rejects a negative radius with a named field" PROPERTIES
                     PASS_REGULAR_EXPRESSION "graspctl plan: object.dimensions.radius")

add_test(NAME "graspctl: forces for the seed posture of Fig. 7.6"
         COMMAND graspctl forces ${PROJECT_SOURCE_DIR}/config/forces/seed_posture_fig7_6.json)
set_tests_properties("graspctl: forces for the seed posture of Fig. 7.6" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"feasible\": true")


# graspctl goal --plan: a plan file made for the object elsewhere is refused by its field before
# anything is sent (exit 1; no graspd is needed to say so).
add_test(NAME "graspctl: goal --plan refuses a plan made for the object at another pose"
         COMMAND sh -c "sed -e 's/position: \\[0.55, 0.0, 0.25\\]/position: [0.56, 0.0, 0.25]/' -e 's#[.][.]/hands/#${PROJECT_SOURCE_DIR}/config/hands/#' ${PROJECT_SOURCE_DIR}/config/scenarios/seed_cylinder_task.yaml > goal_moved.yaml && $<TARGET_FILE:graspctl> goal goal_moved.yaml --plan ${PROJECT_SOURCE_DIR}/tests/planner/reference_plans/seed_cylinder_task.plan.json --connect-timeout 1; test $? -eq 1")
set_tests_properties("graspctl: goal --plan refuses a plan made for the object at another pose" PROPERTIES
                     PASS_REGULAR_EXPRESSION "graspctl goal: --plan [^ ]*seed_cylinder_task.plan.json: object.pose: the plan was made for the object at another pose")
