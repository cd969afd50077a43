apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - models-pvc.yaml
  - detector.yaml
  - segmenter.yaml
  - grasp.yaml
  - orchestrator.yaml
  - network-policy.yaml
# No secret ships here (a literal would be the same token in every cluster): create anypart-token,
# anypart-internal and anypart-tls before applying (orchestrator.yaml's header); pods wait until they exist.
