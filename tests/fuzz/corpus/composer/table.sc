Composer format 2.1 ascii
camera {
  position 10 2 0
  viewDirection -1 0 0
  focalDistance 10
  orthoUp 0 1 0
  verticalFOV 0.7
}
point_light {
  position 4 6 5
  color 1 1 1
}
directional_light {
  direction -0.3 -1 -0.2
  color 0.4 0.4 0.45
}
spot_light {
  position -3 5 3
  direction 0.5 -1 -0.5
  color 0.9 0.8 0.6
  dropOffRate 2
  cutOffAngle 0.6
}
poly_set {
  name "floor"
  numMaterials 1
  material {
    diffColor 0.55 0.5 0.45
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  type POLYSET_QUAD_MESH
  normType PER_FACE_NORMAL
  materialBinding PER_OBJECT_MATERIAL
  hasTextureCoords FALSE
  rowSize 5
  numPolys 16
  poly {
    numVertices 4
    pos -3.2 -1 -3.2
    pos -3.2 -1 -1.6
    pos -1.6 -1 -1.6
    pos -1.6 -1 -3.2
  }
  poly {
    numVertices 4
    pos -1.6 -1 -3.2
    pos -1.6 -1 -1.6
    pos 0 -1 -1.6
    pos 0 -1 -3.2
  }
  poly {
    numVertices 4
    pos 0 -1 -3.2
    pos 0 -1 -1.6
    pos 1.6 -1 -1.6
    pos 1.6 -1 -3.2
  }
  poly {
    numVertices 4
    pos 1.6 -1 -3.2
    pos 1.6 -1 -1.6
    pos 3.2 -1 -1.6
    pos 3.2 -1 -3.2
  }
  poly {
    numVertices 4
    pos -3.2 -1 -1.6
    pos -3.2 -1 0
    pos -1.6 -1 0
    pos -1.6 -1 -1.6
  }
  poly {
    numVertices 4
    pos -1.6 -1 -1.6
    pos -1.6 -1 0
    pos 0 -1 0
    pos 0 -1 -1.6
  }
  poly {
    numVertices 4
    pos 0 -1 -1.6
    pos 0 -1 0
    pos 1.6 -1 0
    pos 1.6 -1 -1.6
  }
  poly {
    numVertices 4
    pos 1.6 -1 -1.6
    pos 1.6 -1 0
    pos 3.2 -1 0
    pos 3.2 -1 -1.6
  }
  poly {
    numVertices 4
    pos -3.2 -1 0
    pos -3.2 -1 1.6
    pos -1.6 -1 1.6
    pos -1.6 -1 0
  }
  poly {
    numVertices 4
    pos -1.6 -1 0
    pos -1.6 -1 1.6
    pos 0 -1 1.6
    pos 0 -1 0
  }
  poly {
    numVertices 4
    pos 0 -1 0
    pos 0 -1 1.6
    pos 1.6 -1 1.6
    pos 1.6 -1 0
  }
  poly {
    numVertices 4
    pos 1.6 -1 0
    pos 1.6 -1 1.6
    pos 3.2 -1 1.6
    pos 3.2 -1 0
  }
  poly {
    numVertices 4
    pos -3.2 -1 1.6
    pos -3.2 -1 3.2
    pos -1.6 -1 3.2
    pos -1.6 -1 1.6
  }
  poly {
    numVertices 4
    pos -1.6 -1 1.6
    pos -1.6 -1 3.2
    pos 0 -1 3.2
    pos 0 -1 1.6
  }
  poly {
    numVertices 4
    pos 0 -1 1.6
    pos 0 -1 3.2
    pos 1.6 -1 3.2
    pos 1.6 -1 1.6
  }
  poly {
    numVertices 4
    pos 1.6 -1 1.6
    pos 1.6 -1 3.2
    pos 3.2 -1 3.2
    pos 3.2 -1 1.6
  }
}
poly_set {
  name "cube"
  numMaterials 1
  material {
    diffColor 0.8 0.2 0.15
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  type POLYSET_FACE_SET
  normType PER_FACE_NORMAL
  materialBinding PER_OBJECT_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 6
  poly {
    numVertices 4
    pos -2.6 -1 1.3
    pos -0.6 -1 1.3
    pos -0.6 1 1.3
    pos -2.6 1 1.3
  }
  poly {
    numVertices 4
    pos -0.6 -1 -0.7
    pos -2.6 -1 -0.7
    pos -2.6 1 -0.7
    pos -0.6 1 -0.7
  }
  poly {
    numVertices 4
    pos -0.6 -1 1.3
    pos -0.6 -1 -0.7
    pos -0.6 1 -0.7
    pos -0.6 1 1.3
  }
  poly {
    numVertices 4
    pos -2.6 -1 -0.7
    pos -2.6 -1 1.3
    pos -2.6 1 1.3
    pos -2.6 1 -0.7
  }
  poly {
    numVertices 4
    pos -2.6 1 1.3
    pos -0.6 1 1.3
    pos -0.6 1 -0.7
    pos -2.6 1 -0.7
  }
  poly {
    numVertices 4
    pos -2.6 -1 -0.7
    pos -0.6 -1 -0.7
    pos -0.6 -1 1.3
    pos -2.6 -1 1.3
  }
}
poly_set {
  name "tetrahedron"
  numMaterials 3
  material {
    diffColor 0.2 0.7 0.3
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  material {
    diffColor 0.9 0.8 0.1
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  material {
    diffColor 0.2 0.3 0.9
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  type POLYSET_TRI_MESH
  normType PER_VERTEX_NORMAL
  materialBinding PER_VERTEX_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 4
  poly {
    numVertices 3
    pos 0.9 -1 2.2
    norm -0.816355 -0.421345 0.39501
    materialIndex 0
    pos 2.5 -1 2.4
    norm 0.762306 -0.369603 0.531304
    materialIndex 1
    pos 1.7 0.6 1.8
    norm 0.0208243 0.999566 -0.0208243
    materialIndex 2
  }
  poly {
    numVertices 3
    pos 2.5 -1 2.4
    norm 0.762306 -0.369603 0.531304
    materialIndex 1
    pos 1.6 -1 0.9
    norm -0.0742156 -0.395817 -0.915326
    materialIndex 2
    pos 1.7 0.6 1.8
    norm 0.0208243 0.999566 -0.0208243
    materialIndex 0
  }
  poly {
    numVertices 3
    pos 1.6 -1 0.9
    norm -0.0742156 -0.395817 -0.915326
    materialIndex 2
    pos 0.9 -1 2.2
    norm -0.816355 -0.421345 0.39501
    materialIndex 0
    pos 1.7 0.6 1.8
    norm 0.0208243 0.999566 -0.0208243
    materialIndex 1
  }
  poly {
    numVertices 3
    pos 0.9 -1 2.2
    norm -0.816355 -0.421345 0.39501
    materialIndex 0
    pos 1.6 -1 0.9
    norm -0.0742156 -0.395817 -0.915326
    materialIndex 2
    pos 2.5 -1 2.4
    norm 0.762306 -0.369603 0.531304
    materialIndex 1
  }
}
poly_set {
  name "ell"
  numMaterials 1
  material {
    diffColor 0.3 0.6 0.8
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  type POLYSET_FACE_SET
  normType PER_FACE_NORMAL
  materialBinding PER_OBJECT_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 1
  poly {
    numVertices 6
    pos -3 -1 -3
    pos 0 -1 -3
    pos 0 0 -3
    pos -2 0 -3
    pos -2 2 -3
    pos -3 2 -3
  }
}
sphere {
  name "egg"
  numMaterials 1
  material {
    diffColor 0.9 0.9 0.85
    ambColor 0.2 0.2 0.2
    specColor 0.5 0.5 0.5
    emisColor 0 0 0
    shininess 0.3
    ktran 0
  }
  origin 1.7 0.3 -1.2
  radius 1
  xaxis 0.866025 0 0.5
  xlength 0.8
  yaxis 0 1 0
  ylength 1.3
  zaxis -0.5 0 0.866025
  zlength 0.8
}
