# Two posts and a 2 m plank across them on open floor, with no graphs at
# all: `cobuild derive` writes them (the plank needs both posts). A robot
# carrying the plank is a 1 m disc round it at any heading; it is placed
# from beside the posts, carried along them.
format_version: 1
name: posts-and-plank
blueprint:
  types:
    post: {box: [0.1, 0.1, 0.5], mass: 1.0}
    plank: {box: [2.0, 0.2, 0.05], mass: 2.0}
  parts:
    - {id: left, type: post, at: [-0.9, 0, 0.25]}
    - {id: right, type: post, at: [0.9, 0, 0.25]}
    - {id: plank, type: plank, at: [0, 0, 0.525]}
site: {min: [-1.5, -1.5], max: [1.5, 1.5]}
depot: [0, -4]
robots: {assembly: 1, delivery: 1, radius: 0.15, reach: 0.6}
