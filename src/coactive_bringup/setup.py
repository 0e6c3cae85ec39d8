# The `coactive` Python package (catkin_python_setup in CMakeLists.txt).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=['coactive'], package_dir={'': 'src'}))
