# One static library per module, in this order: a module includes only modules before it
# (docs/architecture.md; tests/deps/check_module_deps.py reads this list and enforces it).
# Above the engine: validation/src/validate, tools, python.
foreach(module common muscle model io convert skeleton control sim view sweep)
  add_subdirectory(${module})
endforeach()
