# The perception library: experiment files, the staircases and the session plan, the simulated
# observer and the trial log. Pure logic (no GL, no game loop), so its rules are unit-tested on
# their own; `rubble perceive` (modes/) shows the stimuli with the runtime.
add_library(rubble_perception STATIC experiment.cpp staircase.cpp session_plan.cpp session_restore.cpp
                                     simulated_observer.cpp trial_log.cpp)
target_include_directories(rubble_perception PUBLIC ${RUBBLE_GAME_DIR})
target_link_libraries(rubble_perception PUBLIC rubble::core PRIVATE rubble_scenes nlohmann_json::nlohmann_json)
rubble_set_warnings(rubble_perception)
