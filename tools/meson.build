subdir('report')
subdir('cli')
subdir('embedding')
subdir('ros')
