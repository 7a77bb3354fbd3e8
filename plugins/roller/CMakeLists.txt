sixmat_add_plugin(roller SOURCES
  beams.cc
  drive.cc
  roller.cc
  descriptor.cc
  register.cc)
