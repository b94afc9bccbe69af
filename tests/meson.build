subdir('engine')
subdir('tools')
