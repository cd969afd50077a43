# CPU nodes: the base as it is, with a thread count per model server.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources: [../../base]
patches:
  - target: {kind: Deployment, name: anypart-detector}
    patch: |-
      - op: add
        path: /spec/template/spec/containers/0/args/-
        value: "--threads=2"
  - target: {kind: Deployment, name: anypart-segmenter}
    patch: |-
      - op: add
        path: /spec/template/spec/containers/0/args/-
        value: "--threads=2"
  - target: {kind: Deployment, name: anypart-grasp}
    patch: |-
      - op: add
        path: /spec/template/spec/containers/0/args/-
        value: "--threads=2"
