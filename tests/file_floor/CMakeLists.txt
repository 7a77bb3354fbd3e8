# The file floor (support/): reads bounded and of regular files only, writes
# atomic and never through a link or over a special file, the one thread
# check and the one map from failures to exit statuses.
sixmat_add_test(file_floor_test SOURCES file_floor_test.cc LIBS sixmat_support)
