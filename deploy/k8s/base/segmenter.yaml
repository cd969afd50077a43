# AnyPart segmenter: one model backend per pod; a headless Service so gRPC clients (dns:/// +
# round_robin) see every pod; native gRPC probes; scaled by the HPA below.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: anypart-segmenter
  labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
spec:
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
  template:
    metadata:
      labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001, fsGroup: 10001, seccompProfile: {type: RuntimeDefault}}
      containers:
        - name: segmenter
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true, capabilities: {drop: [ALL]}}
          image: anypart/segmenter:0.1.0  # pinned: the release these manifests were written for
          args: ["--host", "0.0.0.0", "--port", "50053", "--backend", "clipseg"]
          ports: [{name: grpc, containerPort: 50053}]
          env:
            - {name: ANYPART_MODELS_DIR, value: /models}
            - {name: HF_HOME, value: /models/hf}
            - {name: HF_HUB_OFFLINE, value: "1"}
            # only callers with the internal token (the orchestrator); plaintext inside the cluster network
            - name: ANYPART_TOKEN
              valueFrom: {secretKeyRef: {name: anypart-internal, key: token}}
            - {name: ANYPART_ALLOW_INSECURE_TOKEN, value: "1"}
          resources:
            requests: {cpu: "1", memory: 4Gi}
            limits: {memory: 8Gi}
          readinessProbe:
            grpc: {port: 50053}
            periodSeconds: 5
          livenessProbe:
            grpc: {port: 50053}
            initialDelaySeconds: 180
            periodSeconds: 20
          startupProbe:
            grpc: {port: 50053}
            failureThreshold: 60
            periodSeconds: 5
          volumeMounts:
            - {name: models, mountPath: /models, readOnly: true}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: tmp
          emptyDir: {medium: Memory, sizeLimit: 64Mi}
        - name: models
          persistentVolumeClaim: {claimName: anypart-models}
---
apiVersion: v1
kind: Service
metadata:
  name: anypart-segmenter
  labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
  ports: [{name: grpc, port: 50053, targetPort: grpc}]
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: anypart-segmenter
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: anypart-segmenter}
  minReplicas: 1
  maxReplicas: 4
  metrics:
    - type: Resource
      resource: {name: cpu, target: {type: Utilization, averageUtilization: 70}}
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: anypart-segmenter
spec:
  maxUnavailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: segmenter}
