subdir('engine')
subdir('hal')
subdir('behaviors')
subdir('sim')
subdir('scenarios')
subdir('tools')
if get_option('fuzz')
  subdir('fuzz')
endif
