# TBB is the one scheduler: OpenCV (Debian's is built with TBB) runs its own parallel loops on
# the same worker pool, so parallelFor and OpenCV together stay within the thread budget.
find_package(TBB REQUIRED)
hominglab_add_library(hl_jobs SOURCES parallel.cpp DEPS Threads::Threads PRIVATE_DEPS TBB::tbb)
