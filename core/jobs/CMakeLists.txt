hominglab_add_library(hl_jobs SOURCES parallel.cpp DEPS Threads::Threads)
