# Fails when a firmware image defines or references a heap allocator or a soft-float helper.
#   cmake -DNM=arm-none-eabi-nm -DIMAGE=board.elf -P image_symbols_check.cmake
# An image is linked with --gc-sections, so a symbol that is still there is reached from reset:
# newlib's malloc arrives only if something calls it, a float helper only if some code uses floats.
if(NOT NM OR NOT IMAGE)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DIMAGE=<elf> -P image_symbols_check.cmake")
endif()
execute_process(COMMAND ${NM} ${IMAGE} OUTPUT_VARIABLE _symbols RESULT_VARIABLE _rc ERROR_VARIABLE _error)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${IMAGE}: ${NM} failed: ${_error}")
endif()

# malloc and friends, their reentrant (_r) and newlib-nano forms, sbrk that feeds them, and every
# operator new and delete (_Znw*, _Zna*, _Zdl*, _Zda*).
set(_heap "^(malloc|calloc|realloc|reallocf|free|memalign|aligned_alloc|posix_memalign|valloc|pvalloc|_malloc_r|_calloc_r|_realloc_r|_free_r|_memalign_r|nano_malloc|nano_free|_sbrk|_sbrk_r|sbrk|__cxa_allocate_exception|_Znw.*|_Zna.*|_Zdl.*|_Zda.*)$")
# The AEABI float and double helpers and libgcc's generic soft-float routines.
set(_float "^(__aeabi_[fd].*|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sd]f[23]|__float(un)?[sdt]i[sd]f|__fix(uns)?[sd]f[sdt]i|__extendsfdf2|__truncdfsf2|__pow[sd]f2)$")

string(REPLACE "\n" ";" _lines "${_symbols}")
set(_heap_found "")
set(_float_found "")
foreach(_line IN LISTS _lines)
  if(_line MATCHES "([^ ]+)$")
    set(_name ${CMAKE_MATCH_1})
    if(_name MATCHES "${_heap}")
      list(APPEND _heap_found ${_name})
    elseif(_name MATCHES "${_float}")
      list(APPEND _float_found ${_name})
    endif()
  endif()
endforeach()
set(_failed FALSE)
if(_heap_found)
  list(REMOVE_DUPLICATES _heap_found)
  list(JOIN _heap_found ", " _names)
  message(SEVERE_ERROR "${IMAGE}: the image references a heap allocator: ${_names} (firmware memory is static; see the .map file for who calls it)")
  set(_failed TRUE)
endif()
if(_float_found)
  list(REMOVE_DUPLICATES _float_found)
  list(JOIN _float_found ", " _names)
  message(SEVERE_ERROR "${IMAGE}: the image links soft-float helpers: ${_names} (the firmware is integer-only)")
  set(_failed TRUE)
endif()
if(_failed)
  message(FATAL_ERROR "${IMAGE}: image symbol check failed")
endif()
message(STATUS "${IMAGE}: no heap allocator, no soft-float helper")
