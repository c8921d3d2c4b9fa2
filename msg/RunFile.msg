# One file of a run directory, relative path and contents (treward sweep: results travel over ROS)
string path
uint8[] data
