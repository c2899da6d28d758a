Composer format 2.1 ascii
poly_set {
  name "p"
  numMaterials 1
  material {
    diffColor 0.8 0.2 0.1
    ambColor 0.2 0.2 0.2
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0 
    ktran 0
  }
  type POLYSET_FACE_SET
  normType PER_FACE_NORMAL
  materialBinding PER_OBJECT_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 1
  poly {
    numVertices 3
    pos 0 0 0
    pos 1e999 0 0
    pos 0 1 0
  }
}
