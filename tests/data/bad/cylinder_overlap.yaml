# The cylinder reaches 2 cm into the block; the square prism inscribed in the
# cylinder (what the loader tests) stops 9.3 mm short of it.
format_version: 1
name: cylinder-overlap
types:
  drum: {cylinder: {radius: 0.1, length: 0.2}, mass: 1.0}
  block: {box: [0.2, 0.2, 0.2], mass: 1.0}
parts:
  - {id: drum, type: drum, at: [0, 0, 0.1], entry: true}
  - {id: block, type: block, at: [0.18, 0, 0.1], entry: true}
