# `radbake flash`'s library without hardware: PICOBOOT commands byte for byte, the flash sequence
# and its failures against a model of the boot ROM's interface, UF2 images, the choice of board.
radbake_test_binary(flash
  SOURCES picoboot_commands_test.cpp flash_image_test.cpp uf2_image_test.cpp usb_boards_test.cpp
  LINKS radbake_flash radbake_transport)
