Composer format 2.1 ascii
camera {
  position 0 0 5
  viewDirection 0 0 -1
  orthoUp 0 1 0
  verticalFOV 0.7
}
