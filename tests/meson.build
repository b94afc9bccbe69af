subdir('engine')
subdir('hal')
subdir('sim')
subdir('tools')
