apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - models-pvc.yaml
  - detector.yaml
  - segmenter.yaml
  - grasp.yaml
  - orchestrator.yaml
  - network-policy.yaml
# The internal token the orchestrator sends and the model services require. Replace the literal
# before deploying (kustomize edit add secret ..., or an overlay's secretGenerator with behavior: replace).
secretGenerator:
  - name: anypart-internal
    literals: [token=change-me-internal-token]
