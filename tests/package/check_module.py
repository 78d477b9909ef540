"""Run by run_package_test.cmake with PYTHONPATH=<prefix>/lib/python3.X/dist-packages only."""
import teleomap

print("data", teleomap.data_dir())
print("module", teleomap.__file__)
print("frames", len(teleomap.load_motion("kite")))
