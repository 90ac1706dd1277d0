# Integration tests start real processes talking DDS on this machine (localhost profile).
tacit_add_test(test_launch SOURCES test_launch.cpp LIBS tacit_dds TIMEOUT 300 LABELS integration)
add_dependencies(test_launch tacit-sim tacit-agent)
