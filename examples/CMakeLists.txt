# Numbered, runnable examples of the library and the protocol.
add_executable(01_stream_recording 01_stream_recording.cpp)
teleomap_target_defaults(01_stream_recording)
target_link_libraries(01_stream_recording PRIVATE teleomap::teleomap fmt::fmt)
