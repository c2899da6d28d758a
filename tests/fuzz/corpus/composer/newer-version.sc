Composer format 3.0 ascii
camera {
  position 0 0 5
  viewDirection 0 0 -1
  focalDistance 5
  orthoUp 0 1 0
  verticalFOV 0.785398
}
