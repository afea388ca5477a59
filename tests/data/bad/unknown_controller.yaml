# A world that names a controller nobody registered.
blueprint: ../../../worlds/examples/tower3.yaml
controller: {name: swarm}
