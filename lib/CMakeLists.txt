# One static library per module. Dependencies run one way (DESIGN.md):
#   common <- muscle <- model <- io <- convert
#   model <- skeleton <- control <- sim <- validate <- sweep <- tools
foreach(module common muscle model io convert skeleton control sim validate sweep)
  add_subdirectory(${module})
endforeach()
