# Numbered, runnable examples of the library and the protocol.
add_executable(01_stream_recording 01_stream_recording.cpp)
teleomap_target_defaults(01_stream_recording)
target_link_libraries(01_stream_recording PRIVATE teleomap::teleomap fmt::fmt)
add_executable(02_alarm_receiver 02_alarm_receiver.cpp)
teleomap_target_defaults(02_alarm_receiver)
target_link_libraries(02_alarm_receiver PRIVATE teleomap::teleomap fmt::fmt nlohmann_json::nlohmann_json)
