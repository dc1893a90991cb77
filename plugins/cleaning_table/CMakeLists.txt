# The cleaning table and its view (table_view.cpp draws it with OpenCV's imgproc).
find_package(OpenCV REQUIRED core imgproc)
irl_add_plugin(cleaning_table SOURCES cleaning_table.cpp table_view.cpp
               LIBRARIES opencv_core opencv_imgproc)
