# A whole state trajectory, row-major T x dim
uint32    dim   # state dimension
float64[] data  # T*dim values, state t at data[t*dim : (t+1)*dim]
