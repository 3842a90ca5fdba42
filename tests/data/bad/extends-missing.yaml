extends: no-such-file.yaml
name: orphan
