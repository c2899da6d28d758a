Composer format 2.0 ascii
poly_set {
  name "old"
  material {
    diffColor 0.5 0.5 0.5
    ambColor 0.1 0.1 0.1
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0
    ktran 0
  }
  type POLYSET_FACE_SET
  normType PER_FACE_NORMAL
  rowSize 0
  numPolys 2
  poly {
    numVertices 3
    pos 0 0 0
    pos 1 0 0
    pos 0 1 0
  }
  poly {
    numVertices 5
    pos 2 0 0
    pos 3 0 0
    pos 3 1 0
    pos 2.5 1.5 0
    pos 2 1 0
  }
}
