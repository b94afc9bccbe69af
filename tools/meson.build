subdir('report')
subdir('cli')
