Composer format 2.1 ascii
poly_set {
  name "p"
  numMaterials 2
  material {
    diffColor 0.8 0.2 0.1
    ambColor 0.2 0.2 0.2
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0 
    ktran 0
  }
  material {
    diffColor 0.8 0.2 0.1
    ambColor 0.2 0.2 0.2
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0 
    ktran 0
  }
  type POLYSET_TRI_MESH
  normType PER_FACE_NORMAL
  materialBinding PER_VERTEX_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 1
  poly {
    numVertices 3
    pos 0 0 0
    materialIndex 0
    pos 1 0 0
    materialIndex 1
    pos 0 1 0
    materialIndex 2
  }
}
