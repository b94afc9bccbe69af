subdir('engine')
subdir('hal')
subdir('tools')
