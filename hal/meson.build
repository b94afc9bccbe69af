hal_dep = declare_dependency(include_directories : inc, dependencies : engine_dep)
