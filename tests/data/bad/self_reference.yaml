# A world whose blueprint is the world file itself.
format_version: 1
name: self-reference
blueprint: self_reference.yaml
