# vkphong_warnings: the warning set every project target compiles with.
add_library(vkphong_warnings INTERFACE)
target_compile_options(vkphong_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
  # `VkFooCreateInfo info{VK_STRUCTURE_TYPE_...};` zero-fills the rest on purpose.
  -Wno-missing-field-initializers)
