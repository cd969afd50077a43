apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - models-pvc.yaml
  - detector.yaml
  - segmenter.yaml
  - grasp.yaml
  - orchestrator.yaml
