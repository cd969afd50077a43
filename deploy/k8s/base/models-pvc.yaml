# The model weights (HF cache at hf/, contact-graspnet/current.pth, VLPart files), mounted read-only.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: anypart-models
spec:
  accessModes: [ReadOnlyMany]
  resources: {requests: {storage: 20Gi}}
