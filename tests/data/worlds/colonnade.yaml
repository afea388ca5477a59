# A colonnade: two rows of five cylinder columns 1 m apart (radius 0.08 m,
# 0.8 m tall), beams from column to column along each row, their ends
# meeting on the columns' tops (each beam rests on half of two tops).
# Cylinders in a run: carried, placed and checked with Bullet's cylinder
# shape; two columns closer than their diameter do not load.
format_version: 1
name: colonnade
blueprint:
  types:
    column: {cylinder: {radius: 0.08, length: 0.8}, mass: 6.0}
    beam: {box: [1.00, 0.16, 0.12], mass: 4.0}
  parts:
    - {id: c0_0, type: column, at: [0.00, 0.00, 0.4]}
    - {id: c0_1, type: column, at: [0.00, 1.00, 0.4]}
    - {id: c1_0, type: column, at: [1.00, 0.00, 0.4]}
    - {id: c1_1, type: column, at: [1.00, 1.00, 0.4]}
    - {id: c2_0, type: column, at: [2.00, 0.00, 0.4]}
    - {id: c2_1, type: column, at: [2.00, 1.00, 0.4]}
    - {id: c3_0, type: column, at: [3.00, 0.00, 0.4]}
    - {id: c3_1, type: column, at: [3.00, 1.00, 0.4]}
    - {id: c4_0, type: column, at: [4.00, 0.00, 0.4]}
    - {id: c4_1, type: column, at: [4.00, 1.00, 0.4]}
    - {id: b0_0, type: beam, at: [0.50, 0.00, 0.86], needs: [c0_0, c1_0]}
    - {id: b0_1, type: beam, at: [0.50, 1.00, 0.86], needs: [c0_1, c1_1]}
    - {id: b1_0, type: beam, at: [1.50, 0.00, 0.86], needs: [c1_0, c2_0]}
    - {id: b1_1, type: beam, at: [1.50, 1.00, 0.86], needs: [c1_1, c2_1]}
    - {id: b2_0, type: beam, at: [2.50, 0.00, 0.86], needs: [c2_0, c3_0]}
    - {id: b2_1, type: beam, at: [2.50, 1.00, 0.86], needs: [c2_1, c3_1]}
    - {id: b3_0, type: beam, at: [3.50, 0.00, 0.86], needs: [c3_0, c4_0]}
    - {id: b3_1, type: beam, at: [3.50, 1.00, 0.86], needs: [c3_1, c4_1]}
