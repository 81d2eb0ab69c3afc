# The Python module: python/hooke (pure Python) around _hooke (pybind11), assembled in
# <build>/python/hooke so that PYTHONPATH=<build>/python makes `import hooke` work, and
# installed into Debian's dist-packages.
# NO_EXTRAS: no link-time optimisation of the one source (the library is not built with it).
pybind11_add_module(_hooke NO_EXTRAS hooke_module.cpp)
target_link_libraries(_hooke PRIVATE hooke hooke_warnings)
set(HOOKE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/hooke)
set_target_properties(_hooke PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HOOKE_PYTHON_DIR})
configure_file(hooke/__init__.py ${HOOKE_PYTHON_DIR}/__init__.py COPYONLY)
set(HOOKE_PYTHON_INSTALL_DIR lib/python3/dist-packages/hooke CACHE PATH
  "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS _hooke LIBRARY DESTINATION ${HOOKE_PYTHON_INSTALL_DIR})
install(FILES hooke/__init__.py DESTINATION ${HOOKE_PYTHON_INSTALL_DIR})
