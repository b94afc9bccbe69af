subdir('report')
subdir('cli')
subdir('embedding')
