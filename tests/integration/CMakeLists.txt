# Integration tests start real processes talking DDS on this machine (localhost profile).
tacit_add_test(test_launch SOURCES test_launch.cpp LIBS tacit_dds TIMEOUT 300 LABELS integration)
add_dependencies(test_launch tacit-sim tacit-agent)
# Lockstep runs under lost samples (tests/integration/test_determinism.cpp).
tacit_add_test(test_determinism SOURCES test_determinism.cpp TIMEOUT 300 LABELS integration)
add_dependencies(test_determinism tacit-sim tacit-agent)
# openpty() (the keyboard trainer on a pseudo-terminal) lives in libutil.
tacit_add_test(test_training SOURCES test_training.cpp LIBS tacit_training_log tacit_dds util TIMEOUT 300
               LABELS integration)
add_dependencies(test_training tacit-sim tacit-agent tacit-teleop)
tacit_add_test(test_experiments SOURCES test_experiments.cpp LIBS tacit_dds TIMEOUT 300
               LABELS integration)
add_dependencies(test_experiments tacit-sim tacit-agent tacit-eval)
# Several hosts (network namespaces the test makes; skipped without root), lossy links, faults.
tacit_add_test(test_multihost SOURCES test_multihost.cpp LIBS tacit_dds tacit_eval_report
               TIMEOUT 600 LABELS integration)
add_dependencies(test_multihost tacit-sim tacit-agent tacit-teleop tacit-viewer)
tacit_add_test(test_hostile SOURCES test_hostile.cpp LIBS tacit_dds TIMEOUT 180 LABELS integration)
add_dependencies(test_hostile tacit-sim tacit-agent)
tacit_add_test(test_security SOURCES test_security.cpp LIBS tacit_dds TIMEOUT 400
               LABELS integration)
add_dependencies(test_security tacit-sim tacit-agent tacit-eval tacit-access)
